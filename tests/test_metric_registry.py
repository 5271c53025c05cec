"""The metric registry (koopsumo/metric_registry.py) and docs/OUTPUTS.md agree: every
registry key is documented there (with the registry's unit where the page's tables give
one), and every key of the page's metrics tables is in the registry or named as no
number per run. The sweep table and the report read the registry."""

from __future__ import annotations

import html
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from koopsumo import metric_registry as registry
from koopsumo.config import load_scenario
from koopsumo.metric_registry import METRICS, NOT_METRICS
from koopsumo.report.html import _delta_class, headline_html
from koopsumo.report.tables import ABSOLUTE, HEADLINE, SWEEP_METRICS, sweep_table
from koopsumo.runtime import run_scenario
from koopsumo.sweeps.results import METRIC_COLUMNS

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "OUTPUTS.md"
#: the page's sections that document metrics (a "## " section with its "### " parts)
METRIC_SECTIONS = ("## metrics.json", "## Flow metrics", "### In metrics.json", "## results.csv")
UNIT_SPELLING = {"–": "-", "count": "-", "m/s²": "m/s^2", "l/100 km": "l/100km"}


def metric_sections(text: str) -> list[str]:
    parts = re.split(r"^(#{2,3} .*)$", text, flags=re.M)
    out, top = [], ""
    for head, body in zip(parts[1::2], parts[2::2], strict=True):
        top = head if head.startswith("## ") else top
        if head.startswith(METRIC_SECTIONS) or (head.startswith("### ") and top.startswith(METRIC_SECTIONS)):
            if not head.startswith("### Class fallback"):
                out.append(body)
    return out


def documented(text: str) -> tuple[dict[str, str | None], set[str]]:
    """(key -> unit, or None where a row gives no unit per key) of the metrics tables'
    first column, and every `name` mentioned anywhere in the metric sections."""
    rows: dict[str, str | None] = {}
    mentioned: set[str] = set()
    for body in metric_sections(text):
        mentioned |= set(re.findall(r"`([A-Za-z0-9_]+)`", body))
        for line in body.splitlines():
            if not line.startswith("| `"):
                continue
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            names = re.findall(r"`([A-Za-z0-9_]+)`", cells[0])
            units = [u.strip() for u in cells[1].split(",")]
            units = units if len(units) == len(names) else units * len(names) if len(units) == 1 else []
            for i, name in enumerate(names):
                rows[name] = UNIT_SPELLING.get(units[i], units[i]) if units else None
    return rows, mentioned


ROWS, MENTIONED = documented(DOC.read_text())


def test_the_parser_reads_the_tables() -> None:
    assert ROWS["v_std"] == "m/s" and ROWS["max_abs_accel"] == "m/s^2" and ROWS["stall_time_s"] == "s"
    assert ROWS["ctrl_solve_p99_ms"] == "ms" and "net_vkt_km" in MENTIONED and "wall_s" in MENTIONED


@pytest.mark.parametrize("key", sorted(METRICS))
def test_every_registry_metric_is_documented_with_its_unit(key: str) -> None:
    assert key in MENTIONED, f"{key}: in koopsumo/metric_registry.py, not in docs/OUTPUTS.md's metric sections"
    if ROWS.get(key) is not None:
        assert ROWS[key] == METRICS[key].unit, (
            f"{key}: unit {METRICS[key].unit!r} in the registry, {ROWS[key]!r} on the page"
        )


def test_every_documented_metric_is_in_the_registry() -> None:
    missing = sorted(k for k in ROWS if k not in METRICS and k not in NOT_METRICS)
    assert not missing, f"documented in docs/OUTPUTS.md, not in koopsumo/metric_registry.py: {missing}"
    assert not NOT_METRICS & set(METRICS)
    stale = sorted(NOT_METRICS - set(ROWS))
    assert not stale, f"NOT_METRICS names keys no table of docs/OUTPUTS.md has: {stale}"


def test_net_keys_in_the_registry_are_the_documented_net_keys() -> None:
    assert {k for k in MENTIONED if k.startswith("net_")} == {k for k in METRICS if k.startswith("net_")}


def test_entries_are_well_formed() -> None:
    for m in METRICS.values():
        assert m.better in ("lower", "higher", "none") and m.label and m.unit and m.description, m
        assert m.unit == m.unit.strip() and m.key == m.key.strip(), m
    assert all(METRICS[k].unit in ("ms", "s", "-") for k in ABSOLUTE)  # timings only


def test_the_sweep_table_and_report_read_the_registry() -> None:
    assert METRIC_COLUMNS == registry.RESULT_COLUMNS
    assert [k for k, _, _ in HEADLINE] == list(registry.HEADLINE)
    assert all(lab == METRICS[k].label and unit == METRICS[k].unit for k, lab, unit in HEADLINE)
    assert SWEEP_METRICS[0] == ("net_throughput_veh_h", "throughput [veh/h]")
    assert ABSOLUTE == {k for k, m in METRICS.items() if not m.relative} and "ctrl_total_median_ms" in ABSOLUTE
    # colour of a change follows the registry's direction
    assert _delta_class("v_std", -1.0) == "better" and _delta_class("net_throughput_veh_h", -1.0) == "worse"
    assert _delta_class("net_cav_control_share", 5.0) == "" and _delta_class("not_a_metric", 5.0) == ""


def test_the_page_names_each_metric_with_its_description() -> None:
    tab = pd.DataFrame(
        [
            {"metric": "v_std", "label": "speed std, pooled", "unit": "m/s", "run": r, "partial": False}
            | {"value": v, "delta_pct": d, "delta": None}
            for r, v, d in (("none", 2.0, None), ("mpc", 1.0, -50.0))
        ]
    )
    page = headline_html(tab, "none")
    assert f'title="v_std: {html.escape(METRICS["v_std"].description)}"' in page
    assert '<span class="better">(-50.0 %)</span>' in page


def test_an_unknown_key_is_refused() -> None:
    with pytest.raises(KeyError, match="v_stdd"):
        registry.keys("v_std", "v_stdd")


def test_the_sweep_summary_gives_no_percentage_for_timings() -> None:
    df = pd.DataFrame(
        {
            "label": ["none", "none", "mpc", "mpc"],
            "seed": [1, 2, 1, 2],
            "v_std": [2.0, 4.0, 1.0, 4.0],
            "ctrl_total_median_ms": [0.01, 0.01, 3.0, 5.0],
        }
    )
    tab = sweep_table(df, None, "label").set_index("label")
    assert tab.loc["mpc", "v_std_delta_pct"] == pytest.approx(-25.0)  # (-50 % + 0 %) / 2, paired by seed
    assert "ctrl_total_median_ms_delta_pct" in tab and np.isnan(tab.loc["mpc", "ctrl_total_median_ms_delta_pct"])
    assert tab.loc["mpc", "ctrl_total_median_ms_mean"] == pytest.approx(4.0)


#: metrics.json entries that docs/OUTPUTS.md names in words, not in a metrics table
IN_WORDS = {"vehicle_order", "events", "error", "controller", "controller_first_error", "out_dir"}


@pytest.mark.parametrize(
    ("scenario", "sets"),
    [
        ("small.yaml", ["duration=6", "controller.type=none"]),  # generated road
        ("ring/ring.yaml", ["duration=20", "sumo.warmup=5", "controller.type=lti_mpc"]),  # own network
    ],
)
def test_a_run_reports_no_metric_outside_the_registry(tmp_path: Path, scenario: str, sets: list[str]) -> None:
    """Every entry of a real run's metrics.json is a registry metric, or documented as no
    number per run (on the generated road a controller's own summary keys would join them:
    ``none`` has none)."""
    off = ["outputs.fcd=false", "outputs.plots=false", "outputs.parquet=false"]
    m = run_scenario(load_scenario(ROOT / "sumo_scenarios" / scenario, sets + off), tmp_path / "run", progress=False)
    assert m["partial"] is False
    assert IN_WORDS <= MENTIONED
    unknown = sorted(k for k in m if k not in METRICS and k not in NOT_METRICS and k not in IN_WORDS)
    assert not unknown, f"metrics.json entries neither in koopsumo/metric_registry.py nor documented: {unknown}"
    assert {"v_std", "net_vkt_km", "flow_v_std", "teleports"} <= set(m)
