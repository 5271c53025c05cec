"""Evaluator and splits (issue 14, item 4): accounting, bad values, in-sample warning,
group-aware splits in evaluation and training, transfer row, defaults, avg definition."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from koopsumo.data.field import read_field_csv
from koopsumo.data.groups import event_groups, field_groups, split_groups
from koopsumo.data.splits import windows_by_split
from koopsumo.evaluate import main as evaluate_main

ROOT = Path(__file__).resolve().parents[1]


def _pair_rows(pid: str, seconds: float, seed: int, gap0: float = 20.0, dropouts: int = 0) -> list[dict]:
    """10 Hz leader/follower samples (follower obeys a linear law); ``dropouts`` 1 s holes."""
    rng = np.random.default_rng(seed)
    n = int(seconds * 10)
    t = np.arange(n) * 0.1
    vl = 12 + 3 * np.sin(2 * np.pi * t / rng.uniform(15, 40))
    v, h = np.empty(n), np.empty(n)
    v[0], h[0] = vl[0], gap0
    for k in range(1, n):
        a = 0.6 * (vl[k - 1] - v[k - 1]) + 0.08 * (h[k - 1] - gap0)
        v[k] = v[k - 1] + 0.1 * a
        h[k] = h[k - 1] + 0.1 * (vl[k - 1] - v[k - 1])
    keep = np.ones(n, bool)
    for j in range(dropouts):
        i0 = int((j + 1) * n / (dropouts + 1))
        keep[i0 : i0 + 10] = False
    acc = np.gradient(v, 0.1)
    return [
        {
            "pair_id": pid,
            "t": t[k],
            "follower_speed": v[k],
            "follower_accel": acc[k],
            "gap": h[k],
            "leader_speed": vl[k],
            "follower_length": "",
            "leader_length": "",
        }
        for k in np.flatnonzero(keep)
    ]


@pytest.fixture(scope="module")
def field_csv(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """12 recordings, each a platoon chain v1-v2, v2-v3 (shared vehicle v2), the first
    pair with 3 drop-outs (4 pieces), plus a far-gap tail that the filter drops."""
    rows: list[dict] = []
    for r in range(12):
        rows += _pair_rows(f"rec{r}_v1-v2_s0", 60.0, r, dropouts=3)
        rows += _pair_rows(f"rec{r}_v2-v3_s0", 30.0, 100 + r)
    rows += _pair_rows("far_v1-v2", 20.0, 999, gap0=150.0)  # not following: every row dropped
    path = tmp_path_factory.mktemp("field") / "pairs.csv"
    pd.DataFrame(rows).to_csv(path, index=False)
    return path


# ---- groups and splits ------------------------------------------------------------------
def test_pieces_and_shared_vehicles_form_one_group(field_csv: Path) -> None:
    ev = read_field_csv(field_csv)
    g = event_groups(ev)
    assert len(set(g.values())) == 12  # 12 recordings, each one group
    for r in range(12):
        members = {e for e, grp in g.items() if f"rec{r}_" in e}
        assert len(members) == 5  # 4 pieces of v1-v2 + 1 of v2-v3
        assert len({g[e] for e in members}) == 1


def test_index_file_vehicles_and_segments() -> None:
    ids = ["field:a_s0:0", "field:a_s1:0", "field:b:0", "field:c:0"]
    g = field_groups(ids)
    assert g["field:a_s0:0"] == g["field:a_s1:0"]  # segments of one pair
    assert g["field:b:0"] != g["field:c:0"]
    real = ROOT.parent / "shared" / "realdata" / "openacc_zalazone_human" / "pairs_index.csv"
    if real.is_file():
        idx = pd.read_csv(real)
        ids = [f"field:{p}:0" for p in idx.pair_id]
        g = field_groups(ids, [real])
        same = g["field:zz_h22_v2-v3_s0:0"] == g["field:zz_h22_v3-v4_s0:0"]  # share veh3 in part22
        other = g["field:zz_h22_v2-v3_s0:0"] != g["field:zz_h26_v2-v3_s0:0"]  # other recording
        assert same and other


def test_no_group_in_two_splits_and_every_split_filled(field_csv: Path) -> None:
    ev = read_field_csv(field_csv)
    w, parts, rep = windows_by_split(ev, seed=0, stride=2)
    g = event_groups(ev)
    seen: dict[str, str] = {}
    for name, part in parts.items():
        assert len(part) > 0
        for e in np.unique(part.event):
            grp = g[part.event_ids[e]]
            assert seen.setdefault(grp, name) == name
    assert sum(len(p) for p in parts.values()) == len(w)
    assert rep["split"]["train"]["groups"] + rep["split"]["val"]["groups"] + rep["split"]["test"]["groups"] == 12


def test_each_source_split_as_alone() -> None:
    groups = {f"field:g{i}:0": f"field:g{i}" for i in range(10)}
    alone = split_groups(groups, seed=3)
    mixed = split_groups({**groups, **{f"sumo:s{i}:1-0": f"sumo:s{i}" for i in range(50)}}, seed=3)
    for k in alone:
        assert alone[k] == {e for e in mixed[k] if e.startswith("field:")}


def test_training_split_is_group_aware(field_csv: Path, tmp_path: Path) -> None:
    from koopsumo.models.config import load_run_config
    from koopsumo.models.training import prepare_data

    cfg_file = tmp_path / "t.yaml"
    cfg_file.write_text(
        f"name: t\nvariant: MLP\ndata: {{type: field, path: {field_csv}, stride: 2}}\n"
        "training: {epochs: 1}\nout_dir: out\n"
    )
    parts, _, desc = prepare_data(load_run_config(cfg_file))
    g = event_groups(read_field_csv(field_csv))
    groups_of = {k: {g[p.event_ids[e]] for e in np.unique(p.event)} for k, p in parts.items()}
    assert not (groups_of["train"] & groups_of["test"]) and not (groups_of["train"] & groups_of["val"])
    assert desc["split_by"].startswith("group") and sum(desc["groups_per_split"].values()) == 12


# ---- CLI ------------------------------------------------------------------------------------
def _run(capsys: pytest.CaptureFixture, args: list[str]) -> tuple[int, str, str]:
    rc = evaluate_main(args)
    out = capsys.readouterr()
    return rc, out.out, out.err


@pytest.mark.parametrize(
    "bad",
    [
        ["--max-windows", "0"],
        ["--max-windows", "-5"],
        ["--stride", "0"],
        ["--calib-windows", "0"],
        ["--split-seed", "-1"],
        ["--max-events", "0"],
        ["--calibrate-on", "nonsense"],
    ],
)
def test_impossible_values_one_line_exit_2(
    bad: list[str], field_csv: Path, tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    out = tmp_path / "o"
    rc, _stdout, err = _run(
        capsys, ["--data", f"field:{field_csv}", "--models-dir", str(tmp_path), "--out", str(out), "--no-plots", *bad]
    )
    assert rc == 2
    assert err.startswith("error: ") and len(err.strip().splitlines()) == 1
    assert "allowed" in err or "expected" in err
    assert not out.exists()  # nothing half written


def test_report_defaults_and_avg_definition(field_csv: Path, tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    (tmp_path / "m").mkdir()
    rc, stdout, err = _run(
        capsys,
        [
            "--data",
            f"field:{field_csv}",
            "--models-dir",
            str(tmp_path / "m"),
            "--out",
            str(tmp_path / "o"),
            "--no-plots",
        ],
    )
    assert rc == 0, err
    assert "rows read" in stdout and "not_following" in stdout and "pieces" in stdout
    assert "dropped" in stdout and "evaluated:" in stdout
    meta = json.loads((tmp_path / "o" / "eval.json").read_text())
    assert meta["data"]["stride"] == 2  # as the project's field evaluation (eval_all.sh)
    assert "--stride 2" in (ROOT / "experiments" / "eval_all.sh").read_text()
    e = meta["report"]["evaluated"]
    assert e["windows"] == e["available"]  # no silent subsample by default
    assert "avg = RMSE pooled over all 15" in stdout and "avg" in meta["columns"]
    assert "warning" not in stdout


def test_cap_is_reported_split_all_warns_and_transfer_row(
    field_csv: Path, tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    other = tmp_path / "other.csv"
    pd.DataFrame([row for r in range(6) for row in _pair_rows(f"o{r}_v1-v2", 30.0, 50 + r, gap0=12.0)]).to_csv(other)
    (tmp_path / "m").mkdir()
    rc, stdout, err = _run(
        capsys,
        [
            "--data",
            f"field:{field_csv}",
            "--models-dir",
            str(tmp_path / "m"),
            "--out",
            str(tmp_path / "o"),
            "--no-plots",
            "--split",
            "all",
            "--max-windows",
            "50",
            "--calibrate-on",
            f"field:{other}",
            "--max-events",
            "20",
        ],
    )
    assert rc == 0, err
    assert "warning: split=all" in stdout
    assert "dropped by --max-windows 50" in stdout and "subset of 20 of the split's" in stdout
    table = pd.read_csv(tmp_path / "o" / "table2.csv", index_col=0)
    assert "IDM (calibrated on other)" in table.index and "IDM (calibrated)" in table.index
    assert not np.allclose(table.loc["IDM (calibrated on other)"], table.loc["IDM (calibrated)"])


def test_mix_source_split_per_source_and_capped_per_source(field_csv: Path, tmp_path: Path) -> None:
    from koopsumo.data.events import write_events
    from koopsumo.data.synthetic import synthetic_events
    from koopsumo.models.config import load_run_config
    from koopsumo.models.training import prepare_data

    syn = synthetic_events(n_events=30, n_steps=120, seed=1)
    syn["event_id"] = [f"sumo:gen{int(e.split(':')[1]) // 3:04d}:{e.split(':')[1]}-0" for e in syn.event_id]
    write_events(syn, tmp_path / "gen.parquet")
    cfg_file = tmp_path / "mix.yaml"
    cfg_file.write_text(
        "name: t\nvariant: MLP\ndata:\n  type: mix\n  path: [sumo:gen.parquet, "
        f"'field:{field_csv}']\n  stride: 2\n  max_train_windows: 150\n"
        "training: {epochs: 1}\nout_dir: out\n"
    )
    cfg = load_run_config(cfg_file)
    assert cfg.data.path[0] == f"sumo:{tmp_path / 'gen.parquet'}"  # resolved after the type
    parts, _, desc = prepare_data(cfg)
    assert desc["sources"]["sumo"]["train"] == 150 and desc["sources"]["field"]["train"] == 150
    alone = windows_by_split(read_field_csv(field_csv), seed=0, stride=2)[1]
    field_test = {
        p.event_ids[e] for p in [parts["test"]] for e in np.unique(p.event) if p.event_ids[e].startswith("field:")
    }
    assert field_test == {alone["test"].event_ids[e] for e in np.unique(alone["test"].event)}


@pytest.mark.parametrize("flag", [["--online"], ["--online-persistence", "0"], ["--online-persistence=0"]])
def test_removed_online_protocol_is_refused(
    flag: list[str], field_csv: Path, tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    args = ["--data", f"field:{field_csv}", "--models-dir", str(tmp_path), "--no-plots", "--out", str(tmp_path / "o")]
    rc, _, err = _run(capsys, [*args, *flag])
    assert rc == 2 and err.startswith(f"error: {flag[0].split('=')[0]}: removed") and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "o").exists()
