"""The shipped models' accuracy checked against their cards (issue #19).

The cards' ``test_metrics`` (paper Table 2 columns) were computed at training time, by
the torch path, on 8000 windows of the test split of the generated SUMO data
(``training_data``: 150 seeded scenarios of ``experiments/data/sumo_generator.yaml``,
split by event with ``split_seed`` 0, a window every 6 steps). That data set is not
shipped but is reproducible: regenerated, it has the card's event statistics, and the
numpy runtime loader gives the card's numbers to 4 decimals on the full 8000 windows.

``tests/data/sumo_test_windows.npz`` holds 600 of those 8000 windows, drawn with a
fixed seed (285 events). This test checks that they are what they claim (every event
is in the test split that the seeded split assigns; the windows of one scenario are
bitwise what the generator produces today), runs them through
:func:`koopsumo.models.loader.load_model` (numpy, no torch) and the evaluator's
``table_row``, and compares with the card.

Tolerance: the card's RMSE within a factor 1.3 either way. Random 500-window subsets of
the 8000 put AdapKoopnet-K's entries at 0.74..1.28 of the full-split value (2.5..97.5 %,
200 draws) and AdapKoopnet's speed entries at 0.91..1.15; a factor 1.3 holds those,
while a broken loader, normalisation or window alignment is off by far more (and loses
the card's ordering against constant speed, also asserted). Not checked: the gap
columns of the learned-decoder AdapKoopnet, whose card values come from a heavy tail of
a few windows (random 600-window subsets give 0.2..2.2 of the card); on the full split
they agree too (docs/MUTATION.md gives the command).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from koopsumo.data.windows import Windows, build_windows, split_event_ids
from koopsumo.models.loader import load_model
from koopsumo.models.metrics import table_row, true_future
from koopsumo.models.reference import constant_speed
from koopsumo.sim.generator import GeneratorConfig, run_scenario, scenario_dict

ROOT = Path(__file__).resolve().parents[1]
MODELS = ROOT / "trained_models"
DATA = Path(__file__).resolve().parent / "data" / "sumo_test_windows.npz"
GEN_YAML = ROOT / "experiments" / "data" / "sumo_generator.yaml"
ALL = ("v_0.6s", "v_1.2s", "v_1.8s", "v_avg", "h_0.6s", "h_1.2s", "h_1.8s", "h_avg")
#: model -> Table 2 entries checked
CHECKED = {"AdapKoopnet-K": ALL, "AdapKoopnet-SI": ALL, "AdapKoopnet": ALL[:4]}
FACTOR = 1.3


def _cfg() -> GeneratorConfig:
    data = yaml.safe_load(GEN_YAML.read_text())
    data.pop("out", None)
    return GeneratorConfig(**data)


def _card(name: str) -> dict:
    return json.loads((MODELS / name / "card.json").read_text())


@pytest.fixture(scope="module")
def windows() -> Windows:
    z = np.load(DATA, allow_pickle=False)
    ids, ev = np.unique(z["event_id"], return_inverse=True)
    return Windows(z["seq"], ev, z["start"], [str(i) for i in ids])


def test_stored_windows_are_test_split_windows_of_the_generator(windows, tmp_path) -> None:
    cfg = _cfg()
    td = _card("AdapKoopnet-K")["training_data"]
    all_ids = [
        f"sumo:gen{k:04d}:{f}-{f - 1}" for k in range(cfg.n_scenarios) for f in range(1, cfg.vehicles_per_scenario + 1)
    ]
    assert len(all_ids) == td["events"]["events"]
    test_ids = split_event_ids(all_ids, td["split_seed"])["test"]
    assert len(test_ids) == td["events_per_split"]["test"]
    assert set(windows.event_ids) <= test_ids
    assert np.all(windows.start % td["stride"] == 0)
    # one scenario regenerated: its stored windows are bitwise the generator's
    k = min(int(e.split(":")[1][3:]) for e in windows.event_ids)
    regen = build_windows(run_scenario(scenario_dict(cfg, k), tmp_path), stride=td["stride"])
    names = np.array(windows.event_ids)[windows.event]
    checked = 0
    for i in np.flatnonzero(np.char.startswith(names.astype(str), f"sumo:gen{k:04d}:")):
        j = np.flatnonzero((np.array(regen.event_ids)[regen.event] == names[i]) & (regen.start == windows.start[i]))
        assert len(j) == 1
        np.testing.assert_array_equal(regen.seq[j[0]], windows.seq[i])
        checked += 1
    assert checked >= 1


@pytest.mark.parametrize("name", list(CHECKED))
def test_shipped_model_matches_its_card(name, windows) -> None:
    card = _card(name)
    assert card["training_data"]["path"] == _card("AdapKoopnet-K")["training_data"]["path"]
    model = load_model(MODELS / name, backend="numpy")
    pred = model.predict(windows.history(), windows.v_leader())
    true = true_future(windows)
    row = table_row(pred, true)
    for key in CHECKED[name]:
        ratio = row[key] / card["test_metrics"][key]
        assert 1 / FACTOR <= ratio <= FACTOR, (name, key, row[key], card["test_metrics"][key])
    # the card's ordering against the trivial predictor (constant speed) holds here too
    const = table_row(constant_speed(windows), true)
    assert row["v_1.8s"] < 0.6 * const["v_1.8s"], (row["v_1.8s"], const["v_1.8s"])
