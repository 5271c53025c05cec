"""One-epoch CPU training smoke test on a tiny config, resume, config validation."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import torch
import yaml

from koopsumo.data.events import write_events
from koopsumo.data.synthetic import synthetic_events
from koopsumo.errors import ConfigError
from koopsumo.models.config import load_run_config
from koopsumo.models.export import load_model
from koopsumo.models.training import train

torch.set_num_threads(1)  # robust on a shared, oversubscribed CPU


def _config(tmp: Path, **over: object) -> Path:
    write_events(synthetic_events(12, 70), tmp / "events.parquet")
    cfg = {
        "name": "tiny",
        "variant": "AdapKoopnet",
        "model": {"d_model": 16, "d_att": 4, "n_heads": 2},
        "data": {
            "type": "events",
            "path": "events.parquet",
            "stride": 2,
            "max_train_windows": 64,
            "max_eval_windows": 64,
        },
        "training": {"epochs": 1, "lr": 1e-3, "batch_size": 32, "seed": 0},
        "out_dir": "models",
        "work_dir": "work",
    }
    cfg.update(over)
    p = tmp / "train.yaml"
    p.write_text(yaml.safe_dump(cfg))
    return p


def test_one_epoch_smoke_and_resume(tmp_path: Path) -> None:
    cfg_path = _config(tmp_path)
    out = train(load_run_config(cfg_path), command="pytest smoke")
    card = json.loads((out / "card.json").read_text())
    assert card["variant"] == "AdapKoopnet" and card["command"] == "pytest smoke"
    assert card["training"]["epochs_done"] == 1 and len(card["training"]["log"]) == 1
    assert set(card["test_metrics"]) >= {"v_0.6s", "v_1.8s", "v_avg", "h_avg", "windows"}
    assert card["training_data"]["windows"]["train"] == 64
    em = load_model(out, backend="numpy")
    assert em.d == 16 and em.C.shape == (3, 16)
    # resume: a second epoch continues from the saved state, not from scratch
    out2 = train(load_run_config(cfg_path, {"training.epochs": 2}), resume=True, command="pytest resume")
    card2 = json.loads((out2 / "card.json").read_text())
    log = card2["training"]["log"]
    assert [e["epoch"] for e in log] == [1, 2]
    assert log[0] == card["training"]["log"][0]


def test_seeded_training_is_reproducible(tmp_path: Path) -> None:
    cfg_path = _config(tmp_path, variant="Koopnet", work_dir="w1")
    a = json.loads((train(load_run_config(cfg_path)) / "card.json").read_text())
    cfg_path = _config(tmp_path, variant="Koopnet", work_dir="w2")
    b = json.loads((train(load_run_config(cfg_path)) / "card.json").read_text())
    assert a["training"]["log"][0]["L_P"] == pytest.approx(b["training"]["log"][0]["L_P"], rel=1e-6)


@pytest.mark.parametrize(
    "over, msg",
    [
        ({"variant": "BigKoop"}, "unknown variant"),
        ({"bogus": 1}, "bogus"),
        ({"training": {"epochs": 0}}, "epochs"),
        ({"data": {"type": "ftp", "path": "x"}}, "data.type"),
    ],
)
def test_config_validation(tmp_path: Path, over: dict, msg: str) -> None:
    with pytest.raises(ConfigError, match=msg):
        load_run_config(_config(tmp_path, **over))


def test_card_states_the_trained_and_checked_horizon_and_loss_options(tmp_path: Path) -> None:
    over = {
        "variant": "AdapKoopnet-K",
        "training": {"epochs": 1, "batch_size": 32, "loss_es_weights": [1, 1, 0], "drop_losses": ["L_E"]},
    }
    card = json.loads((train(load_run_config(_config(tmp_path, **over))) / "card.json").read_text())
    hz = card["horizon"]
    assert hz["trained_for"]["steps"] == card["F"] == 15
    assert hz["trained_for"]["seconds"] == pytest.approx(15 * 0.12)
    assert hz["trained_for"]["es_weights_h_v_dv"] == [1, 1, 0]
    assert hz["checked_for"]["seconds"] == [0.6, 1.2, 1.8]
    assert set(card["training"]["log"][0]) >= {"L_P"} and "L_E" not in card["training"]["log"][0]
    with pytest.raises(ConfigError, match="loss_es_weights"):
        load_run_config(_config(tmp_path, training={"epochs": 1, "loss_es_weights": [1, -1, 0]}))
    with pytest.raises(ConfigError, match="drop_losses"):
        load_run_config(_config(tmp_path, training={"epochs": 1, "drop_losses": ["L_P"]}))


def test_spectral_penalty_pulls_a_s_eigenvalues_within_the_bound() -> None:
    from dataclasses import replace

    from koopsumo.models.koopnet import build_model
    from koopsumo.models.spec import VARIANTS

    torch.manual_seed(0)
    model = build_model(replace(VARIANTS["AdapKoopnet-KD"], d_model=16, d_koop=8))
    with torch.no_grad():  # one learned row with a self-gain of 1.05: an eigenvalue beyond 1
        model.A.free.zero_()
        model.A.free[-1, -1] = 1.05
    assert float(model.spectral_excess(1.0).detach()) == pytest.approx(0.05**2, rel=1e-3)
    assert float(model.spectral_excess(1.1).detach()) == 0.0
    opt = torch.optim.Adam([model.A.free], lr=1e-3)
    for _ in range(200):
        opt.zero_grad()
        (100 * model.spectral_excess(0.998)).backward()
        opt.step()
    assert float(torch.linalg.eigvals(model.A.weight.detach().double()).abs().max()) < 1.0


def test_spectral_penalty_in_training_and_a_longer_loss_horizon(tmp_path: Path) -> None:
    from koopsumo.models.training import prepare_data

    over = {
        "variant": "AdapKoopnet-K",
        "model": {"d_model": 16, "d_att": 4, "n_heads": 2, "F": 20},
        "training": {"epochs": 1, "batch_size": 32, "drop_losses": ["L_E"], "spectral_penalty": 10},
    }
    cfg = load_run_config(_config(tmp_path, **over))
    parts, _, _ = prepare_data(cfg)
    assert parts["train"].F == 20  # windows as long as the trained spec's F (model overrides included)
    card = json.loads((train(cfg) / "card.json").read_text())
    assert card["F"] == card["horizon"]["trained_for"]["steps"] == 20
    assert card["training"]["spectral_penalty"] == 10 and card["training"]["spectral_max"] == 1.0
    assert 0 < card["training"]["log"][0]["rho_A"] < 2
    with pytest.raises(ConfigError, match="spectral_penalty is only for Koopman models"):
        load_run_config(_config(tmp_path, variant="MLP", training={"epochs": 1, "spectral_penalty": 1}))
    with pytest.raises(ConfigError, match="spectral_penalty"):
        load_run_config(_config(tmp_path, training={"epochs": 1, "spectral_penalty": -1}))
