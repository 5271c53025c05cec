"""The evaluator at any horizon (issue 28 item 1, issue 29 item 3): today's numbers kept,
long windows, rollouts past the networks' 15 steps, the controller's horizon, bad values."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from eval_fixture import MODELS, write_field_csv

from koopsumo import DT
from koopsumo.data.field import read_field_csv
from koopsumo.data.splits import windows_by_split
from koopsumo.data.windows import extend_future, future_mask
from koopsumo.evaluate import main as evaluate_main
from koopsumo.models.metrics import rmse_per_step, true_future

ROOT = Path(__file__).resolve().parents[1]
REF = ROOT / "tests" / "data" / "eval_reference"
TRAINED = ROOT / "trained_models"


@pytest.fixture(scope="module")
def fixture_csv(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return write_field_csv(tmp_path_factory.mktemp("evalfix") / "fixture.csv")


def _need(*names: str) -> list[Path]:
    paths = [TRAINED / n for n in names]
    if not all((p / "card.json").is_file() for p in paths):
        pytest.skip("shipped models missing")
    return paths


def test_same_numbers_as_version_0_5_at_the_old_horizons(fixture_csv: Path, tmp_path: Path) -> None:
    """Every model kind and the reference rows, on the fixture, equal the tables that the
    evaluator of 0.5.0 wrote (tests/data/eval_reference, 4 and 5 decimals)."""
    from koopsumo.models.evaluation import evaluate

    table = evaluate(_need(*MODELS), "field", str(fixture_csv), tmp_path / "o", plots=False)
    ref = pd.read_csv(REF / "table2.csv", index_col=0)
    assert list(table.index) == list(ref.index)
    for col in ref.columns:
        np.testing.assert_allclose(table[col].to_numpy(), ref[col].to_numpy(), atol=5.1e-5, err_msg=col)
    assert {"v_3.6s", "v_6.0s", "h_3.6s", "h_6.0s"} <= set(table.columns)
    per_step = pd.read_csv(tmp_path / "o" / "per_step.csv", index_col=0)
    ref_steps = pd.read_csv(REF / "per_step.csv", index_col=0)
    assert len(per_step) == 50  # 6.0 s
    np.testing.assert_allclose(per_step.loc[1:15, ref_steps.columns].to_numpy(), ref_steps.to_numpy(), atol=5.1e-6)


def test_long_windows_keep_the_short_ones_and_mark_the_unmeasured(fixture_csv: Path) -> None:
    events = read_field_csv(fixture_csv)
    w = windows_by_split(events, seed=0, stride=2)[0]
    long = extend_future(w, events, 50)
    assert long.seq.shape[1] == w.P + 50 and len(long) == len(w)
    np.testing.assert_array_equal(long.seq[:, : w.P + w.F], w.seq)  # the first P + 15 steps are the windows'
    lens = events.groupby("event_id", sort=False).size()
    piece_len = lens.loc[[w.event_ids[e] for e in w.event]].to_numpy()
    np.testing.assert_array_equal(long.n_future, np.minimum(piece_len - w.start - w.P, 50))
    assert (long.n_future < 50).any() and (long.n_future == 50).any()
    true = true_future(long)
    assert np.array_equal(np.isfinite(true[:, :, 1]), future_mask(long))
    # an unmeasured step is left out of the RMSE, a wrong prediction at a measured one is not
    pred = np.where(np.isfinite(true), true, 99.0)
    assert np.allclose(rmse_per_step(pred, true)["v"], 0.0)
    pred[np.flatnonzero(long.n_future == 50)[0], 49, 1] += 1.0
    assert rmse_per_step(pred, true)["v"][49] > 0


def test_koopman_rollout_past_15_steps_is_the_mpc_linear_rollout(fixture_csv: Path) -> None:
    """Step 50 of the evaluator's prediction = s(T+k) = A s + B v_l from the exported
    (numpy) model, as the controller's predictor rolls it."""
    from koopsumo.data.windows import Normalizer
    from koopsumo.models.export import load_torch_model
    from koopsumo.models.loader import load_model
    from koopsumo.models.metrics import predict_physical

    (md,) = _need("AdapKoopnet-K3")
    events = read_field_csv(fixture_csv)
    w = extend_future(windows_by_split(events, seed=0, stride=20)[0], events, 50)
    w = w.subset(np.flatnonzero(w.n_future == 50)[:40])
    model, card = load_torch_model(md)
    pred = predict_physical(model, Normalizer.from_dict(card["normalization"]), w)
    m = load_model(md, backend="numpy")
    s = m.encode(w.history().astype(np.float64))
    vl = w.v_leader().astype(np.float64)
    for f in range(50):
        s = s @ m.A.T + vl[:, f : f + 1] @ m.B.T
    np.testing.assert_allclose(pred[:, 49], s @ m.C.T, rtol=1e-3, atol=2e-3)


def test_mlp_chained_past_its_horizon(fixture_csv: Path) -> None:
    from koopsumo.data.windows import Normalizer
    from koopsumo.models.export import load_torch_model
    from koopsumo.models.metrics import predict_physical

    (md,) = _need("MLP-wide")
    events = read_field_csv(fixture_csv)
    w15 = windows_by_split(events, seed=0, stride=10)[0]
    w = extend_future(w15, events, 37)  # not a whole number of blocks
    model, card = load_torch_model(md)
    norm = Normalizer.from_dict(card["normalization"])
    long, short = predict_physical(model, norm, w), predict_physical(model, norm, w15)
    assert long.shape == (len(w), 37, 3) and np.isfinite(long).all()
    np.testing.assert_allclose(long[:, :15], short, rtol=1e-5, atol=1e-5)  # block 1: the model's own
    # block 2 starts from block 1's last prediction: continuous, no jump back to the data
    full = np.flatnonzero(w.n_future == 37)
    jump = np.abs(long[full, 15, 1] - long[full, 14, 1]).mean()
    step = np.abs(np.diff(long[full, :15, 1], axis=1)).mean()
    assert jump < 5 * step + 0.05, (jump, step)


def _run(capsys: pytest.CaptureFixture, args: list[str]) -> tuple[int, str, str]:
    rc = evaluate_main(args)
    out = capsys.readouterr()
    return rc, out.out, out.err


@pytest.mark.parametrize("bad", [["0"], ["-1.2"], ["0.5"], ["1.2", "nan"], ["120"], ["69.96"]])
def test_bad_horizons_one_line_exit_2(
    bad: list[str], fixture_csv: Path, tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    (tmp_path / "m").mkdir()
    out = tmp_path / "o"
    args = ["--data", f"field:{fixture_csv}", "--models-dir", str(tmp_path / "m"), "--out", str(out), "--no-plots"]
    rc, _, err = _run(capsys, [*args, "--horizons", *bad])
    assert rc == 2, err
    assert err.startswith("error: --horizons") and len(err.strip().splitlines()) == 1
    assert "allowed" in err
    assert not out.exists()  # nothing half written


def test_controller_horizon_is_read_at_run_time(
    fixture_csv: Path, tmp_path: Path, capsys: pytest.CaptureFixture, monkeypatch: pytest.MonkeyPatch
) -> None:
    from koopsumo import evaluate as ev
    from koopsumo.control.adapkooppc.settings import AdapKoopPCSettings

    assert ev.controller_horizon() == pytest.approx(AdapKoopPCSettings().horizon * DT)
    (tmp_path / "m").mkdir()
    base = ["--data", f"field:{fixture_csv}", "--models-dir", str(tmp_path / "m"), "--no-plots"]
    monkeypatch.setattr(ev, "controller_horizon", lambda: 25 * DT)  # as if the default were 25 steps
    rc, stdout, err = _run(capsys, [*base, "--out", str(tmp_path / "o"), "--horizons", "0.6"])
    assert rc == 0, err
    table = pd.read_csv(tmp_path / "o" / "table2.csv", index_col=0)
    assert [c for c in table.columns if c.startswith("v_")] == ["v_0.6s", "v_3.0s", "v_avg"]
    meta = json.loads((tmp_path / "o" / "eval.json").read_text())
    assert meta["controller_horizon_s"] == pytest.approx(3.0)
    assert meta["report"]["horizons"]["3.0s"]["windows"] > 0 and "3.0s (" in stdout


def test_idm_calibration_cached_per_data_and_settings(fixture_csv: Path) -> None:
    from koopsumo.models import reference as R

    w = windows_by_split(read_field_csv(fixture_csv), seed=0, stride=4)[1]["train"]
    R._IDM_CACHE.clear()
    p1, _ = R.calibrate_idm_cached(w, max_windows=300)
    p2, _ = R.calibrate_idm_cached(w, max_windows=300)
    assert len(R._IDM_CACHE) == 1 and np.array_equal(p1, p2)
    np.testing.assert_array_equal(p1, R.calibrate_idm(w, max_windows=300)[0])
    R.calibrate_idm_cached(w, max_windows=200)  # other settings: a new fit
    other = w.subset(np.arange(len(w)))
    other.seq = other.seq.copy()
    other.seq[0, 0, 0] += 1.0  # other data: a new fit
    R.calibrate_idm_cached(other, max_windows=300)
    assert len(R._IDM_CACHE) == 3
