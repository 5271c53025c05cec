"""Model room structure: one encoder declaration that every backend follows, specs and
runtime without torch, model lookup (shipped names, user paths first), portable cards,
no import cycles inside koopsumo/models."""

from __future__ import annotations

import ast
import json
import shutil
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from koopsumo.errors import ConfigError
from koopsumo.models.layout import encoder_layout
from koopsumo.models.lookup import resolve_model, shipped_models
from koopsumo.models.spec import VARIANTS, sinusoidal_encoding

ROOT = Path(__file__).resolve().parents[1]
KOOPMAN = [k for k, v in VARIANTS.items() if v.kind == "koopman"]
SMALL = dict(d_model=32, d_att=8, n_heads=4)


def _small(name: str):
    torch = pytest.importorskip("torch")
    from koopsumo.models.koopnet import build_model

    torch.manual_seed(0)
    return build_model(replace(VARIANTS[name], **SMALL)).eval()


@pytest.mark.parametrize("name", KOOPMAN)
def test_torch_module_follows_the_layout(name):
    """Every declared tensor is in the torch state dict with its shape, and every
    encoder tensor of the torch module is declared."""
    m = _small(name)
    lay = encoder_layout(m.spec)
    state = {k: tuple(v.shape) for k, v in m.state_dict().items()}
    for t, shape in lay.tensors().items():
        assert state.get(t) == shape, (t, state.get(t), shape)
    not_encoder = ("A.", "B.", "C.", "dec.", "le_w")
    undeclared = [k for k in state if not k.startswith(not_encoder) and k not in lay.tensors()]
    assert undeclared == []


@pytest.mark.parametrize("name", [k for k in KOOPMAN if VARIANTS[k].linear_decoder])
def test_numpy_and_fast_encoders_read_exactly_the_layout(name, tmp_path):
    from koopsumo.data.windows import Normalizer
    from koopsumo.models.export import save_model
    from koopsumo.models.fast_encoder import FastEncoder
    from koopsumo.models.loader import load_model, read_weights

    m = _small(name)
    norm = Normalizer(
        np.array([20.0, 30.0, 0.1, 0.0, 4.6]), np.array([8.0, 15.0, 1.0, 0.5, 1.0]), np.array([15.0, 8.0, 1.0]), 8.0
    )
    m.set_normalization(norm.x_mean, norm.x_std, norm.es_scale)
    path = save_model(m, tmp_path / name, {"normalization": norm.to_dict()})
    loaded = load_model(path, backend="numpy")
    lay = encoder_layout(loaded.card["spec"])
    assert loaded._np_enc.used == set(lay.tensors())
    fast = FastEncoder(read_weights(path), loaded.card["spec"], norm.x_mean, norm.x_std)
    assert fast.used == set(lay.tensors())
    # a tensor of the wrong shape is refused by name
    w = read_weights(path)
    first = next(iter(lay.tensors()))
    w[first] = np.zeros((1, 1), np.float32)
    from koopsumo.errors import DataError
    from koopsumo.models.numpy_encoder import NumpyEncoder

    with pytest.raises(DataError, match=first.replace(".", r"\.")):
        NumpyEncoder(w, loaded.card["spec"])


def test_one_sinusoidal_table():
    torch = pytest.importorskip("torch")
    from koopsumo.models.blocks import InputTemporalEmbedding

    ite = InputTemporalEmbedding(5, 16, 31)
    np.testing.assert_array_equal(ite.te.numpy(), sinusoidal_encoding(32, 16))
    assert torch.is_tensor(ite.te)


_RUNTIME = r"""
import builtins, sys
real_import = builtins.__import__
def guarded(name, *a, **k):
    if name == "torch" or name.startswith("torch."):
        raise ImportError("torch blocked by the test")
    return real_import(name, *a, **k)
builtins.__import__ = guarded
import numpy as np
from koopsumo.control.adapkooppc import AdapKoopPC
from koopsumo.observation import Observation
c = AdapKoopPC({"model": "AdapKoopnet-K"}, None)
n = 5
is_cav = np.array([False, True, False, False, True, False])
feat = np.stack([np.full(n + 1, 25.0), np.full(n + 1, 35.0), np.zeros(n + 1), np.zeros(n + 1),
                 np.full(n + 1, 4.24)], axis=1)
hist = np.repeat(feat[:, None, :], 31, axis=1)
hist[:, :, 0] += np.linspace(-1, 1, 31)
gap = np.full(n + 1, 35.0); gap[0] = np.nan
obs = Observation(t=10.0, dt=0.12, ids=[f"v{i}" for i in range(n + 1)], is_cav=is_cav,
                  vtype=["car"] * (n + 1), length=np.full(n + 1, 4.24), pos=-40.0 * np.arange(n + 1),
                  speed=np.full(n + 1, 25.0), accel=np.zeros(n + 1), gap=gap, dv=np.zeros(n + 1),
                  history=hist, speed_history=hist[:, :, 0].copy())
c.reset(obs)
cmd = c.act(obs)
assert set(cmd) == {"v1", "v4"} and all(np.isfinite(list(cmd.values()))), cmd
assert c.model.backend == "numpy"
bad = sorted(m for m in sys.modules if m == "torch" or m.startswith("torch."))
print("TORCH_MODULES", bad)
"""


def test_runtime_loads_shipped_model_and_steps_without_torch(tmp_path):
    """A shipped model by its bare name, one controller step, torch unimportable."""
    r = subprocess.run([sys.executable, "-c", _RUNTIME], cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]
    assert "TORCH_MODULES []" in r.stdout


def test_lookup_bare_names_prefix_case_and_alias():
    k = resolve_model("AdapKoopnet-K")
    assert k.name == "AdapKoopnet-K" and (k / "card.json").is_file()
    assert resolve_model("trained_models/AdapKoopnet-K") == k
    assert resolve_model("adapkoopnet-k") == k
    assert resolve_model("AdapKoopnet-S").name == "AdapKoopnet-SI"  # former name
    assert "_dev_random" not in shipped_models() and "AdapKoopnet-K" in shipped_models()


def test_lookup_user_paths_win(tmp_path, monkeypatch):
    mine = tmp_path / "trained_models" / "AdapKoopnet-K"
    shutil.copytree(ROOT / "trained_models" / "AdapKoopnet-K", mine)
    monkeypatch.chdir(tmp_path)
    assert resolve_model("AdapKoopnet-K") == tmp_path / "trained_models" / "AdapKoopnet-K"
    other = tmp_path / "yamls"
    (other / "trained_models").mkdir(parents=True)
    shutil.copytree(mine, other / "trained_models" / "AdapKoopnet-K")
    assert resolve_model("AdapKoopnet-K", [other]) == other / "trained_models" / "AdapKoopnet-K"
    assert resolve_model(str(mine)) == mine


def test_lookup_error_lists_shipped_names(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(ConfigError) as e:
        resolve_model("NoSuchModel", what="controller.params.model")
    msg = str(e.value)
    assert msg.startswith("controller.params.model: 'NoSuchModel' not found") and "AdapKoopnet-K" in msg
    assert "\n" not in msg


def test_shipped_cards_carry_no_machine_paths():
    for card in sorted((ROOT / "trained_models").glob("*/card.json")):

        def walk(o, where, card=card):
            if isinstance(o, dict):
                for k, v in o.items():
                    walk(v, f"{where}.{k}")
            elif isinstance(o, list):
                for v in o:
                    walk(v, where)
            elif isinstance(o, str):
                assert not o.startswith(("/", "~")) and ":\\" not in o, (card, where, o)

        walk(json.loads(card.read_text()), card.parent.name)


def test_save_model_writes_portable_paths(tmp_path):
    from koopsumo.data.windows import Normalizer
    from koopsumo.models.export import save_model
    from koopsumo.models.loader import read_card

    norm = Normalizer(np.zeros(5), np.ones(5), np.ones(3), 1.0)
    data = tmp_path / "cache" / "events.parquet"
    card = {
        "normalization": norm.to_dict(),
        "training_data": {"path": str(data), "more": ["/elsewhere/x.csv"]},
        "training": {"init_from": str(tmp_path / "trained_models" / "AdapKoopnet")},
    }
    out = save_model(_small("Koopnet"), tmp_path / "trained_models" / "K", card)
    got = read_card(out)
    assert got["training_data"] == {"path": "cache/events.parquet", "more": ["x.csv"]}
    assert got["training"]["init_from"] == "trained_models/AdapKoopnet"
    # a mix's TYPE:PATH[,PATH] items, dict keys, and data beside the project (../shared)
    side = tmp_path.parent / "shared" / "a.csv"
    card["training_data"] = {"path": [f"sumo:{data}", f"field:{side},{side}"], "generators": {str(data): None}}
    got = read_card(save_model(_small("Koopnet"), tmp_path / "trained_models" / "K2", card))
    assert got["training_data"]["path"] == ["sumo:cache/events.parquet", "field:../shared/a.csv,../shared/a.csv"]
    assert got["training_data"]["generators"] == {"cache/events.parquet": None}


def _imports(path: Path, pkg: str) -> set[str]:
    """koopsumo modules imported by a file, at any depth (function-level included)."""
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            out.add(node.module)
            out.update(f"{node.module}.{a.name}" for a in node.names)
        elif isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
    return {m for m in out if m.startswith(pkg)}


def test_models_package_has_no_import_cycle():
    files = {
        f"koopsumo.models.{p.stem}": p for p in (ROOT / "koopsumo" / "models").glob("*.py") if p.stem != "__init__"
    }
    graph = {m: {d for d in _imports(p, "koopsumo.models.") if d in files and d != m} for m, p in files.items()}
    state: dict[str, int] = {}

    def visit(m: str, stack: list[str]) -> None:
        state[m] = 1
        for d in graph[m]:
            assert state.get(d) != 1, " -> ".join(stack + [m, d])
            if d not in state:
                visit(d, stack + [m])
        state[m] = 2

    for m in graph:
        if m not in state:
            visit(m, [])


def test_specs_and_loader_import_without_torch():
    code = (
        "import sys\nimport koopsumo.models.spec, koopsumo.models.layout, koopsumo.models.loader, "
        "koopsumo.models.lookup, koopsumo.models.config\nprint('torch' in sys.modules)"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and r.stdout.strip() == "False", r.stderr[-1000:]
