"""The report's headline table, from hand derivations: the change against the baseline
wherever the baseline stands, a controller time as a difference (not a percentage),
throughput n/a when no vehicle left, partial runs marked; and a damaged input is one
line, exit 2."""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd
import pytest

from koopsumo.report.html import headline_html
from koopsumo.report.load import Run
from koopsumo.report.tables import headline_table, sweep_table


def run(name: str, v_std: float, ms: float, arrived: int = 3, thr: float = 120.0, partial: bool = False) -> Run:
    m = {
        "v_std": v_std,
        "controller_ms": {"total": {"median": ms}},
        "net_arrived": arrived,
        "net_throughput_veh_h": thr,
        "controller": name,
        "partial": partial,
    }
    return Run(path=Path(name), name=name, metrics=m, traj=pd.DataFrame())


def cell(tab: pd.DataFrame, metric: str, r: str, col: str):
    return tab[(tab["metric"] == metric) & (tab["run"] == r)][col].iloc[0]


@pytest.mark.parametrize("order", [(0, 1, 2), (1, 0, 2), (2, 1, 0)])
def test_delta_is_against_the_baseline_wherever_it_stands(order):
    runs = [run("a", 2.0, 5.0), run("base", 4.0, 0.002), run("c", 5.0, 1.0)]
    shuffled = [runs[i] for i in order]
    tab = headline_table(shuffled, runs[1])
    # hand: (2 - 4) / 4 = -50 %, (5 - 4) / 4 = +25 %, the baseline itself: none
    assert cell(tab, "v_std", "a", "delta_pct") == pytest.approx(-50.0)
    assert cell(tab, "v_std", "c", "delta_pct") == pytest.approx(25.0)
    assert pd.isna(cell(tab, "v_std", "base", "delta_pct"))
    assert (tab["baseline"][tab["metric"] == "v_std"] == 4.0).all()
    html = headline_html(tab, "base")
    assert "base (baseline)" in html and html.count("(baseline)") == 1
    assert "(-50.0 %)" in html and "(+25.0 %)" in html


def test_controller_time_is_a_difference_not_a_percentage():
    base = run("none", 1.0, 0.002)
    tab = headline_table([base, run("mpc", 1.0, 0.62)], base)
    assert pd.isna(cell(tab, "ctrl_total_median_ms", "mpc", "delta_pct"))
    assert cell(tab, "ctrl_total_median_ms", "mpc", "delta") == pytest.approx(0.618)
    html = headline_html(tab, "none")
    assert "(+0.618 ms)" in html and "%)" not in html.split("controller time")[1]


def test_throughput_is_na_when_no_vehicle_left_and_partial_runs_are_marked():
    base = run("base", 1.0, 0.0, arrived=0, thr=0.0)
    other = run("p", 1.0, 0.0, arrived=0, thr=0.0, partial=True)
    tab = headline_table([base, other], base)
    assert "net_throughput_veh_h" not in set(tab["metric"])  # n/a for every run: row left out
    tab = headline_table([base, run("q", 1.0, 0.0, arrived=2, thr=60.0)], base)
    assert math.isnan(cell(tab, "net_throughput_veh_h", "base", "value"))
    html = headline_html(headline_table([base, other], base), "base")
    assert "p <span class=worse>(partial: ended early)</span>" in html


def test_sweep_delta_paired_by_seed():
    df = pd.DataFrame({"label": ["none", "none", "mpc", "mpc"], "seed": [1, 2, 1, 2], "v_std": [2.0, 4.0, 1.0, 4.0]})
    tab = sweep_table(df, None, "label").set_index("label")
    # hand: seed 1: (1 - 2) / 2 = -50 %, seed 2: 0 % -> mean -25 %, std (n-1) 35.355 %
    assert tab.loc["mpc", "v_std_delta_pct"] == pytest.approx(-25.0)
    assert tab.loc["mpc", "v_std_delta_pct_std"] == pytest.approx(math.sqrt(2 * 25.0**2))
    assert tab.loc["mpc", "v_std_mean"] == pytest.approx(2.5) and tab.loc["none", "v_std_delta_pct"] == 0.0


@pytest.mark.parametrize("content", [b"", b"\x00\x01\xff\xfe binary", b"\xff\xd8\xff\xe0"])
def test_damaged_results_csv_is_one_line(tmp_path, capsys, content):
    from koopsumo.report.cli import main

    (tmp_path / "sw").mkdir()
    (tmp_path / "sw" / "results.csv").write_bytes(content)
    assert main([str(tmp_path / "sw"), "--out", str(tmp_path / "r.html")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error: ") and "\n" not in err and "results.csv" in err
    assert not (tmp_path / "r.html").exists()


def test_run_without_trajectories_is_one_line(tmp_path, capsys):
    from koopsumo.report.cli import main

    (tmp_path / "r").mkdir()
    (tmp_path / "r" / "metrics.json").write_text('{"partial": false, "v_std": 1.0}')
    assert main([str(tmp_path / "r"), "--out", str(tmp_path / "x.html")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error: ") and "\n" not in err and "no trajectories.csv" in err


def test_table_columns_and_values_by_hand():
    base, other = run("base", 4.0, 1.0), run("p", 2.0, 3.0, partial=True)
    tab = headline_table([base, other], base)
    assert list(tab.columns) == [
        "metric",
        "label",
        "unit",
        "run",
        "controller",
        "partial",
        "value",
        "baseline",
        "delta_pct",
        "delta",
    ]
    row = tab[(tab["metric"] == "v_std") & (tab["run"] == "p")].iloc[0]
    assert (row["controller"], bool(row["partial"]), row["value"], row["baseline"]) == ("p", True, 2.0, 4.0)
    assert row["delta"] == pytest.approx(-2.0) and row["unit"] == "m/s"
    assert pd.isna(cell(tab, "v_std", "base", "delta")) and not cell(tab, "v_std", "base", "partial")
    empty = headline_table([Run(path=Path("x"), name="x", metrics={}, traj=pd.DataFrame())], base)
    assert len(empty) == 0 and list(empty.columns) == list(tab.columns)


def test_non_finite_values_and_zero_baselines():
    base = run("base", 0.0, 1.0)
    tab = headline_table([base, run("inf", math.inf, 1.0), run("one", 1.0, 1.0)], base)
    assert pd.isna(cell(tab, "v_std", "inf", "value"))  # inf is no value
    assert pd.isna(cell(tab, "v_std", "one", "delta_pct"))  # no % of a zero baseline
    from koopsumo.report.tables import delta_pct

    assert delta_pct(3.0, 1.0) == pytest.approx(200.0) and delta_pct(-3.0, -1.0) == pytest.approx(-200.0)
    assert delta_pct(None, 1.0) is None and delta_pct(1.0, None) is None and delta_pct(1.0, 0.0) is None


def test_baseline_group_by_name_or_by_controller():
    from koopsumo.report.tables import baseline_group

    df = pd.DataFrame({"label": ["x", "y", "z"], "controller": ["mpc", "none", "none"]})
    assert baseline_group(df, "label") == "y"  # the first group whose controller is none
    assert baseline_group(pd.DataFrame({"label": ["a", "none"]}), "label") == "none"
    assert baseline_group(pd.DataFrame({"label": ["a", "b"], "controller": ["m", "n"]}), "label") is None
    assert baseline_group(pd.DataFrame({"label": ["a", "b"]}), "label") is None


def test_sweep_table_keeps_group_order_and_pools_without_seeds():
    df = pd.DataFrame(
        {
            "label": ["z", "z", "none", "none"],
            "vehicles.penetration": [0.5, 0.5, 0.5, 0.5],
            "v_std": [3.0, "n/a", 2.0, 4.0],
            "h_std": [1.0, 1.0, 0.0, 0.0],
        },
        index=[10, 11, 12, 13],
    )  # an index that is not 0..n-1
    tab = sweep_table(df, "vehicles.penetration", "label")
    assert list(tab.columns[:3]) == ["label", "vehicles.penetration", "n"]
    assert list(tab["label"]) == ["z", "none"] and list(tab["n"]) == [2, 2]  # first seen first, not sorted
    z = tab.set_index("label").loc["z"]
    assert z["v_std_mean"] == pytest.approx(3.0)  # 'n/a' is no number
    # no seed column: each run against the baseline group's mean, 3.0 -> (3 - 3) / 3 = 0 %
    assert z["v_std_delta_pct"] == pytest.approx(0.0)
    # a zero baseline (h_std 0): +inf and -inf alike are no percentage
    assert pd.isna(z["h_std_delta_pct"])
    neg = df.assign(h_std=[-1.0, -1.0, 0.0, 0.0])
    assert pd.isna(sweep_table(neg, "vehicles.penetration", "label").set_index("label").loc["z", "h_std_delta_pct"])
